# The x86-64 microarchitecture level Plume is compiled for (the psABI levels: v1 is SSE2,
# v2 adds SSE4.2 and POPCNT, v3 AVX2, FMA and BMI2, v4 AVX-512). The per-particle kernels
# (fields, integrators, collisions) vectorise to the level's width, and v3's 32-bit integer
# multiply serves curl noise's hashes: at v3, W3/curl steps 2.5x and W5 1.7x as fast as at
# v1 on the machine README.md's figures come from. The particle kernels give the same bits
# at any level: operations stay IEEE-rounded in source order (-ffp-contract=off keeps v3's
# FMA from fusing them, CompilerOptions.cmake); Eigen's own sums (the implicit solver's)
# may take another order at another vector width.
#
# "host", the default, is the highest of v1-v3 the configuring machine runs. v4 is there to
# be asked for: GCC 12's AVX-512 intrinsic headers raise false -Wmaybe-uninitialized
# warnings in Eigen's reductions (GCC bug 105593, fixed in GCC 13), over a thousand a build.
# A binary stops with SIGILL on a machine below its level, so whoever builds Plume for
# others' machines names their oldest level.
set(PLUME_X86_64_LEVEL host CACHE STRING
    "x86-64 level to compile for: v1, v2, v3, v4, or host (the highest of v1-v3 this machine runs)")
set_property(CACHE PLUME_X86_64_LEVEL PROPERTY STRINGS host v1 v2 v3 v4)

# The CPU flags (/proc/cpuinfo's names) each level needs beyond the one below it. v3 also
# needs LZCNT ("abm" or "lzcnt"), which some hypervisors leave out of the list while the
# CPU has it; a host without it gets its level less LZCNT (-mno-lzcnt), never an instruction that
# would run as BSR and give a different count.
set(plume_x86_64_v2_flags cx16 lahf_lm popcnt pni sse4_1 sse4_2 ssse3)
set(plume_x86_64_v3_flags avx avx2 bmi1 bmi2 f16c fma movbe xsave)

# The highest level of v1-v3 whose flags this machine's first CPU lists, and in
# `<out>_without_lzcnt` whether it lists no LZCNT; v1 where it cannot tell (no
# /proc/cpuinfo, or a cross build).
function(plume_host_x86_64_level out)
  set(level v1)
  set(${out}_without_lzcnt FALSE PARENT_SCOPE)
  if(NOT CMAKE_CROSSCOMPILING AND EXISTS /proc/cpuinfo)
    file(STRINGS /proc/cpuinfo plume_cpu_flags REGEX "^flags[ \t]*:" LIMIT_COUNT 1)
    string(REGEX REPLACE "^flags[ \t]*:" "" plume_cpu_flags "${plume_cpu_flags}")
    separate_arguments(plume_cpu_flags UNIX_COMMAND "${plume_cpu_flags}")
    foreach(candidate v2 v3)
      foreach(flag IN LISTS plume_x86_64_${candidate}_flags)
        if(NOT flag IN_LIST plume_cpu_flags)
          set(${out} ${level} PARENT_SCOPE)
          return()
        endif()
      endforeach()
      set(level ${candidate})
    endforeach()
    if(NOT "abm" IN_LIST plume_cpu_flags AND NOT "lzcnt" IN_LIST plume_cpu_flags)
      set(${out}_without_lzcnt TRUE PARENT_SCOPE)
    endif()
  endif()
  set(${out} ${level} PARENT_SCOPE)
endfunction()

if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(plume_x86_64_level ${PLUME_X86_64_LEVEL})
  set(plume_x86_64_level_without_lzcnt FALSE)
  if(plume_x86_64_level STREQUAL "host")
    plume_host_x86_64_level(plume_x86_64_level)
  endif()
  if(NOT plume_x86_64_level MATCHES "^v[1-4]$")
    message(FATAL_ERROR "PLUME_X86_64_LEVEL is \"${PLUME_X86_64_LEVEL}\": it must be v1, v2, v3, v4 or host")
  endif()
  set(plume_march -march=x86-64-${plume_x86_64_level})
  if(plume_x86_64_level MATCHES "^v[34]$" AND plume_x86_64_level_without_lzcnt)
    list(APPEND plume_march -mno-lzcnt)
  endif()
  string(JOIN " " plume_march_text ${plume_march})
  message(STATUS "Plume compiles for x86-64-${plume_x86_64_level} (PLUME_X86_64_LEVEL=${PLUME_X86_64_LEVEL}): ${plume_march_text}")
  if(NOT plume_x86_64_level STREQUAL "v1")
    target_compile_options(plume_options INTERFACE ${plume_march})
  endif()
endif()
