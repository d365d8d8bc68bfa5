# Run after lcm-gen on its C++ headers (lcmtypes/CMakeLists.txt). lcm-gen 1.3/1.4 decodes a
# string as a 32-bit length L and then assign(buf, L - 1) after checking only L > bytes left: a
# length of 0 or below (any bytes in a corrupt or hostile log) makes L - 1 a huge size or, for
# INT_MIN, a signed overflow and a 2 GB read past the buffer (found by scripts/fuzz game_log). A
# valid string always has L >= 1 (its terminating NUL), so each check becomes L < 1 || L > left.
# The build fails if a header decodes a string (`.assign(`) and holds no check to harden: a new
# lcm-gen that writes the decoder differently must be looked at, not silently left open.
cmake_minimum_required(VERSION 3.16)
file(GLOB headers "${DIR}/rcll/*.hpp")
foreach(h ${headers})
  file(READ "${h}" text)
  # a field's length is __<field>_len__, an array element's __elem_len
  string(REGEX REPLACE "if\\((__[A-Za-z0-9_]*len_*) > maxlen - pos\\) return -1"
         "if(\\1 < 1 || \\1 > maxlen - pos) return -1" hardened "${text}")
  string(FIND "${text}" ".assign(" decodes_string)
  string(FIND "${hardened}" " < 1 || __" checked)
  if(NOT decodes_string EQUAL -1 AND checked EQUAL -1)
    message(FATAL_ERROR "lcmtypes/harden.cmake: ${h} decodes a string but holds no length check to harden")
  endif()
  if(NOT hardened STREQUAL text)
    file(WRITE "${h}" "${hardened}")
  endif()
endforeach()
