#pragma once
// How an effect's particles combine with what is behind them: additive light for fire and
// sparks, alpha blending (premultiplied, back to front) for smoke and snow.
#include <string_view>

namespace plume {

enum class BlendMode { additive, alpha };

constexpr std::string_view name(BlendMode m) { return m == BlendMode::additive ? "additive" : "alpha"; }

}  // namespace plume
