#include "core/colliders/contact_sink.hpp"

namespace plume {

bool react_to_impact(const ContactSink& sink, std::size_t i, std::uint32_t collider, const Impact& impact,
                     ParticleState& state, std::uint8_t* dying) noexcept {
  sink.buffer->record({sink.first + i, collider, impact.speed, impact.point, impact.normal, sink.serial[i]});
  const ContactReaction& reaction = sink.reaction;
  if (!(impact.speed >= reaction.min_speed)) return false;
  if (reaction.kill) dying[i] = 1;
  if (!reaction.stick) return false;
  state.position = impact.point;
  state.velocity = Vec3f::Zero();
  sink.inverse_mass[i] = 0.0f;
  return true;
}

}  // namespace plume
