#pragma once
// Plume's public API in one include: the World and everything its signatures name.
#include <plume/world.hpp>
