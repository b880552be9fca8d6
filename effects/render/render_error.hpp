#pragma once
// The renderer's errors are the public RenderError.
#include <plume/render_error.hpp>
