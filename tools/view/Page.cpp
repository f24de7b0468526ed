#include "tools/view/Page.h"

#include <zlib.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/Errors.h"

namespace unbolt::view {

std::string threeDir() {
    const char* env = std::getenv("UNBOLT_THREE_DIR");
    return env && *env ? std::string(env) : std::string("/usr/share/javascript/three");
}

namespace {
std::string readThree(const std::string& relative) {
    const std::string file = threeDir() + "/" + relative;
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw InputError(file, "cannot be read (three.js from Debian's libjs-three)",
                         "install it: apt-get install libjs-three (tools/install-deps.sh), or set UNBOLT_THREE_DIR");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
}  // namespace

std::string threeScripts() {
    std::string scripts = readThree("build/three.min.js");
    return scripts + "\n;\n" + readThree("examples/js/controls/OrbitControls.js") + "\n";
}

std::string base64(std::string_view bytes) {
    static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    std::size_t i = 0;
    for (; i + 2 < bytes.size(); i += 3) {
        const auto v = (std::uint32_t(std::uint8_t(bytes[i])) << 16) | (std::uint32_t(std::uint8_t(bytes[i + 1])) << 8) |
                       std::uint8_t(bytes[i + 2]);
        for (int s : {18, 12, 6, 0}) out.push_back(kAlphabet[(v >> s) & 63]);
    }
    if (i < bytes.size()) {
        std::uint32_t v = std::uint32_t(std::uint8_t(bytes[i])) << 16;
        if (i + 1 < bytes.size()) v |= std::uint32_t(std::uint8_t(bytes[i + 1])) << 8;
        out.push_back(kAlphabet[(v >> 18) & 63]);
        out.push_back(kAlphabet[(v >> 12) & 63]);
        out.push_back(i + 1 < bytes.size() ? kAlphabet[(v >> 6) & 63] : '=');
        out.push_back('=');
    }
    return out;
}

std::string deflateBase64(std::string_view bytes) {
    uLongf size = compressBound(static_cast<uLong>(bytes.size()));
    std::string packed(size, '\0');
    if (compress2(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(bytes.data()),
                  static_cast<uLong>(bytes.size()), Z_BEST_COMPRESSION) != Z_OK)
        throw std::runtime_error("zlib compress2 failed");
    packed.resize(size);
    return base64(packed);
}

std::string inflateBase64(std::string_view text) {
    std::string packed;
    std::uint32_t acc = 0;
    int bits = 0;
    for (char c : text) {
        int v = c >= 'A' && c <= 'Z'   ? c - 'A'
                : c >= 'a' && c <= 'z' ? c - 'a' + 26
                : c >= '0' && c <= '9' ? c - '0' + 52
                : c == '+'             ? 62
                : c == '/'             ? 63
                                       : -1;
        if (c == '=') break;
        if (v < 0) throw InputError("base64", "unexpected character");
        acc = (acc << 6) | static_cast<std::uint32_t>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            packed.push_back(static_cast<char>((acc >> bits) & 0xff));
        }
    }
    z_stream z{};
    if (inflateInit(&z) != Z_OK) throw std::runtime_error("zlib inflateInit failed");
    z.next_in = reinterpret_cast<Bytef*>(packed.data());
    z.avail_in = static_cast<uInt>(packed.size());
    std::string out;
    char buf[1 << 15];
    int rc = Z_OK;
    while (rc == Z_OK) {
        z.next_out = reinterpret_cast<Bytef*>(buf);
        z.avail_out = sizeof buf;
        rc = inflate(&z, Z_NO_FLUSH);
        out.append(buf, sizeof buf - z.avail_out);
    }
    inflateEnd(&z);
    if (rc != Z_STREAM_END) throw InputError("deflate data", "malformed or truncated");
    return out;
}

std::string scriptSafe(std::string json) {
    for (std::size_t at = json.find("</"); at != std::string::npos; at = json.find("</", at + 3)) json.insert(at + 1, "\\");
    return json;
}

std::string htmlEscape(std::string_view text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out.push_back(c);
        }
    }
    return out;
}

std::string fillTemplate(std::string_view text, const std::map<std::string, std::string>& slots) {
    std::string out;
    std::map<std::string, int> used;
    std::size_t from = 0;
    while (true) {
        const std::size_t open = text.find("@@", from);
        if (open == std::string_view::npos) break;
        const std::size_t close = text.find("@@", open + 2);
        if (close == std::string_view::npos) break;
        const std::string name(text.substr(open + 2, close - open - 2));
        const auto it = slots.find(name);
        if (it == slots.end()) throw std::logic_error("page template slot @@" + name + "@@ has no value");
        out.append(text.substr(from, open - from));
        out.append(it->second);
        ++used[name];
        from = close + 2;
    }
    out.append(text.substr(from));
    for (const auto& [name, value] : slots)
        if (!used.count(name)) throw std::logic_error("page template has no slot @@" + name + "@@");
    return out;
}

}  // namespace unbolt::view
