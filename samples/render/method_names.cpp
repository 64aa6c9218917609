#include "renderer.h"

namespace svgen {

const char* methodName(ShadowMethod m) {
    switch (m) {
        case ShadowMethod::Auto: return "auto";
        case ShadowMethod::ZFail: return "zfail";
        case ShadowMethod::ZPass: return "zpass";
        case ShadowMethod::CpuZFail: return "cpu-zfail";
        case ShadowMethod::VertexNormal: return "vertex-normal";
        case ShadowMethod::ShadowMap: return "shadowmap";
    }
    return "?";
}

bool parseMethodName(const std::string& name, ShadowMethod& out) {
    for (ShadowMethod m : {ShadowMethod::Auto, ShadowMethod::ZFail, ShadowMethod::ZPass, ShadowMethod::CpuZFail, ShadowMethod::VertexNormal,
                           ShadowMethod::ShadowMap})
        if (name == methodName(m)) return out = m, true;
    return false;
}

}  // namespace svgen
