#include "load_guard.h"

#include <cctype>
#include <new>

namespace svgen {

std::string oneLine(const std::string& text) {
    std::string out;
    bool space = false;
    for (char c : text) {
        if (std::isspace(static_cast<unsigned char>(c))) {
            space = !out.empty();
            continue;
        }
        if (space) out += ' ';
        space = false;
        out += c;
    }
    return out;
}

bool guardedLoad(const std::string& path, Scene& scene, std::string& error, const std::function<void(Scene&)>& parse) {
    try {
        Scene loaded;
        parse(loaded);
        scene = std::move(loaded);
        error.clear();
        return true;
    } catch (const LoadError& e) {
        error = e.what();
    } catch (const std::bad_alloc&) {
        error = "cannot load '" + path + "': out of memory";
    } catch (const std::exception& e) {
        error = "cannot load '" + path + "': " + oneLine(e.what());
    }
    return false;
}

}  // namespace svgen
