#pragma once
// How an effect's particles combine with what is behind them, kept for the renderer:
// additive light for fire and sparks, alpha blending (premultiplied, back to front) for
// smoke and snow.
#include <array>
#include <string_view>

#include "effects/scene/named_choice.hpp"

namespace plume {

enum class BlendMode { additive, alpha };

inline constexpr std::array<NamedChoice<BlendMode>, 2> kBlendModes = {{
    {"additive", BlendMode::additive},
    {"alpha", BlendMode::alpha},
}};

constexpr std::string_view name(BlendMode m) { return m == BlendMode::additive ? "additive" : "alpha"; }

}  // namespace plume
