# Every target of ours builds with these warnings; none may be left (DESIGN section 7).
add_library(smc_warnings INTERFACE)
target_compile_options(smc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                              -Wold-style-cast -Wcast-align -Woverloaded-virtual)
if(SMC_WERROR)
  target_compile_options(smc_warnings INTERFACE -Werror)
endif()
