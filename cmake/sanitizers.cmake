# -DSMC_SANITIZE=address,undefined (the CI build) or thread. Applies to every target in the tree.
if(SMC_SANITIZE)
  message(STATUS "stereomocap: building with -fsanitize=${SMC_SANITIZE}")
  add_compile_options(-fsanitize=${SMC_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SMC_SANITIZE})
  # Under -fsanitize GCC 12 reports -Wmaybe-uninitialized inside libstdc++'s <regex> (the std::function copies
  # of its automaton's states), never in our code; the build without sanitizers keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
