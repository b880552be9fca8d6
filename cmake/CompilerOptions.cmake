# Compiler settings every Plume target shares through plume::options.
add_library(plume_options INTERFACE)
add_library(plume::options ALIAS plume_options)
target_compile_options(plume_options INTERFACE
  -Wall -Wextra -pedantic
  # Keep a*b+c as two rounded operations everywhere, so results do not change with the
  # compiler's choice to fuse them: part of Plume's bit-identical-state promise.
  -ffp-contract=off
  # Plume never reads floating-point exception flags or errno after maths calls. Saying so
  # lets the compiler evaluate both sides of a select and use the sqrt instruction, which is
  # what vectorises the branch-free kernels (collisions, fields). Unlike -ffast-math this
  # changes no result: every operation is still IEEE-rounded and in source order.
  -fno-trapping-math -fno-math-errno)
target_include_directories(plume_options INTERFACE ${PROJECT_SOURCE_DIR})

if(PLUME_SANITIZE_ADDRESS AND PLUME_SANITIZE_THREAD)
  message(FATAL_ERROR "PLUME_SANITIZE_ADDRESS and PLUME_SANITIZE_THREAD exclude each other")
endif()
if(PLUME_SANITIZE_ADDRESS)
  target_compile_options(plume_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(plume_options INTERFACE -fsanitize=address,undefined)
endif()
if(PLUME_SANITIZE_THREAD)
  target_compile_options(plume_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(plume_options INTERFACE -fsanitize=thread)
endif()
