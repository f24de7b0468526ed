# tools/view/: the self-contained HTML pages `unbolt view` (a plan, a disassembly) and `unbolt report` (a bench)
# write. The page templates (templates/*) are compiled into the library; three.js is read at run time from
# Debian's libjs-three (/usr/share/javascript/three, or $UNBOLT_THREE_DIR) and inlined into every view.html.
find_package(ZLIB REQUIRED)

set(VIEW_TEMPLATES view.html view.js report.html report.js page.css)
set(VIEW_TEMPLATE_FILES)
foreach(t ${VIEW_TEMPLATES})
    list(APPEND VIEW_TEMPLATE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/templates/${t})
endforeach()
set(VIEW_TEMPLATES_CPP ${CMAKE_CURRENT_BINARY_DIR}/Templates.cpp)
string(REPLACE ";" "," VIEW_TEMPLATE_NAMES "${VIEW_TEMPLATES}")
add_custom_command(
    OUTPUT ${VIEW_TEMPLATES_CPP}
    COMMAND ${CMAKE_COMMAND} -DOUT=${VIEW_TEMPLATES_CPP} -DDIR=${CMAKE_CURRENT_SOURCE_DIR}/templates
            -DNAMES=${VIEW_TEMPLATE_NAMES} -P ${CMAKE_CURRENT_SOURCE_DIR}/Embed.cmake
    DEPENDS ${VIEW_TEMPLATE_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/Embed.cmake
    COMMENT "Embedding the view and report templates" VERBATIM)

add_library(unbolt_view STATIC
    Page.cpp
    MeshPack.cpp
    PlannerFile.cpp
    ViewPage.cpp
    ReportPage.cpp
    ${VIEW_TEMPLATES_CPP}
)
add_library(unbolt::view ALIAS unbolt_view)
target_include_directories(unbolt_view PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(unbolt_view PUBLIC unbolt::core nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB)
