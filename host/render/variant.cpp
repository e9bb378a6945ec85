#include "render/variant.h"

namespace rt {

std::string_view variantName(Variant v) {
    return visitVariant(v, [](auto row) { return decltype(row)::name; });
}

}  // namespace rt
