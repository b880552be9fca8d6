#pragma once
// Trail ribbons' GLSL (3.30 core): vertices built on the CPU (trail_ribbons.hpp) carry a
// position, a premultiplied colour and `edge`, -1 and +1 on the ribbon's two borders, so
// the ribbon is soft across its width, (1 - edge^2), as a sprite is across its disc.
#include <string_view>

namespace plume::shaders {

inline constexpr std::string_view kTrailVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 premultiplied;
layout(location = 2) in float edge;
uniform mat4 view_projection;
out vec4 light;
out float across;
void main() {
  gl_Position = view_projection * vec4(position, 1.0);
  light = premultiplied;
  across = edge;
}
)";

inline constexpr std::string_view kTrailFragment = R"(#version 330 core
in vec4 light;
in float across;
out vec4 colour;
void main() { colour = light * (1.0 - across * across); }
)";

}  // namespace plume::shaders
