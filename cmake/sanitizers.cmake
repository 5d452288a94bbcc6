# -DSMC_SANITIZE=address,undefined (the CI build) or thread. Applies to every target in the tree.
if(SMC_SANITIZE)
  message(STATUS "stereomocap: building with -fsanitize=${SMC_SANITIZE}")
  add_compile_options(-fsanitize=${SMC_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${SMC_SANITIZE})
endif()
