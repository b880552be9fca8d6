#pragma once
// Flocking: Reynolds' boids (1987). Each boid steers by what it sees of the flockmates
// within r, three rules summed into an acceleration:
//   separation  a_s = a sum_j x_ij / |x_ij|^2     away from crowding, harder the closer
//   alignment   a_a = b (mean_j v_j - v_i)        towards the neighbours' heading
//   cohesion    a_c = c (mean_j x_j - x_i)        towards the neighbours' centre
// with x_ij = x_i - x_j. Steering is a choice, not a push, so it ignores mass; pinned boids
// (1/m = 0) stay put. A boid's speed is then held to max_speed (the interaction step clamps
// |v| after the kick), Reynolds' limit that keeps steering from accelerating a flock forever.
// The kernel is core/forces/interaction_kernels.hpp's.

namespace plume {

struct Flocking {
  float radius = 1.0f;       // m, how far a boid sees
  float separation = 1.0f;   // a, m^3/s^2
  float alignment = 1.0f;    // b, 1/s
  float cohesion = 1.0f;     // c, 1/s^2
  float max_speed = 5.0f;    // m/s
};

}  // namespace plume
