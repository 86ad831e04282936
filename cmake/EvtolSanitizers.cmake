# EVTOL_SANITIZE turns on AddressSanitizer and UndefinedBehaviorSanitizer for every target.
if(EVTOL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# EVTOL_FUZZ (clang): every target gets libFuzzer's coverage instrumentation and the sanitizers;
# the fuzz targets themselves link libFuzzer's main (fuzz/CMakeLists.txt).
if(EVTOL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "EVTOL_FUZZ needs clang (the fuzz preset sets it)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
