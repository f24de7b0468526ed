# unbolt::registry — every planner by name (name -> factory) and configurePlanner, on top of the planners and
# the baselines.
add_library(unbolt_registry PlannerRegistry.cpp ConfigurePlanner.cpp PlannerParams.cpp)
add_library(unbolt::registry ALIAS unbolt_registry)
target_include_directories(unbolt_registry PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(unbolt_registry PUBLIC unbolt::baselines unbolt::planners unbolt::core unbolt::ompl)
