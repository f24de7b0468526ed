#pragma once
// What every page of tools/view shares: its templates (compiled in), three.js from Debian's libjs-three, data
// compressed and base64-encoded for embedding, and filling a template's @@NAME@@ slots.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace unbolt::view {

/// A file of tools/view/templates/ (view.html, view.js, report.html, report.js, page.css); InputError for
/// another name.
std::string_view templateText(const std::string& name);

/// The folder of Debian's libjs-three: $UNBOLT_THREE_DIR when set, else /usr/share/javascript/three.
std::string threeDir();
/// three.min.js and the OrbitControls of its examples, concatenated: the scripts every view.html inlines.
/// InputError naming the missing file when libjs-three is not installed.
std::string threeScripts();

/// RFC 4648 base64 of `bytes`.
std::string base64(std::string_view bytes);
/// zlib-compressed (RFC 1950, what the browser's DecompressionStream("deflate") reads) then base64.
std::string deflateBase64(std::string_view bytes);
/// The inverse of deflateBase64 (tests; InputError on malformed input).
std::string inflateBase64(std::string_view text);

/// JSON text made safe inside <script type="application/json">: every "</" is written "<\/" (the same string
/// to a JSON parser).
std::string scriptSafe(std::string json);

/// `text` with & < > " escaped for HTML text and attributes.
std::string htmlEscape(std::string_view text);

/// `text` with every @@NAME@@ replaced by slots[NAME]; std::logic_error for a slot the template lacks or a
/// @@NAME@@ without a value (a template and its writer disagree).
std::string fillTemplate(std::string_view text, const std::map<std::string, std::string>& slots);

}  // namespace unbolt::view
