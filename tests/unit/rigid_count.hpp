#pragma once
// The number of rigid-body particles a scene's text generates on one rank: the unit tests of
// mesh bodies compare it with the primitives' and with the analytic volumes.
#include <cstddef>
#include <string>

#include "tsunagi/config.hpp"
#include "tsunagi/lattice.hpp"
#include "tsunagi/particles.hpp"
#include "tsunagi/scene.hpp"

namespace tsunagi {

/// `name`: the file name that error messages give the scene text.
inline std::size_t rigidCount(const std::string& yaml, const std::string& name = "scene.yaml") {
  const SceneSpec s = parseScene(Config::fromString(yaml, name));
  Particles p;
  generateParticles(s, 0, 1, p);
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) n += p.kind[i] == Kind::Rigid;
  return n;
}

}  // namespace tsunagi
