#pragma once
// A linked OpenGL shader program from vertex and fragment source, owned; needs a current
// context (GlContext).
#include <string_view>

namespace plume {

class GlProgram {
 public:
  // Throws RenderError with the compiler's log when a stage does not compile or link;
  // `name` says which program in the message.
  GlProgram(std::string_view name, std::string_view vertex_source, std::string_view fragment_source);
  ~GlProgram();
  GlProgram(const GlProgram&) = delete;
  GlProgram& operator=(const GlProgram&) = delete;

  void use() const;
  // The location of a uniform the program declares; throws RenderError for one it lacks.
  [[nodiscard]] int uniform(const char* name) const;

 private:
  unsigned id_ = 0;
};

}  // namespace plume
