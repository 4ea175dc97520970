// The translation unit behind the precompiled headers of the top-level CMakeLists.txt: it only
// gives CMake a target to build them for. It defines nothing.
