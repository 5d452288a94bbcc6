# End-to-end tests: they run the real `stereomocap` binary as a user would and check its outputs.
add_executable(cli_e2e_tests cli_test.cpp accuracy_test.cpp run_command.cpp)
target_link_libraries(cli_e2e_tests PRIVATE smc_capture smc_stereo nlohmann_json::nlohmann_json GTest::gtest_main
                                            GTest::gmock smc_warnings)
target_include_directories(cli_e2e_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(cli_e2e_tests PRIVATE SMC_BINARY="$<TARGET_FILE:stereomocap>"
                                                 SMC_BUNDLED_RECORDING="${PROJECT_SOURCE_DIR}/recordings/sample")
add_dependencies(cli_e2e_tests stereomocap)
gtest_discover_tests(cli_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e TIMEOUT 900)

# The live server (issue 3): node's test runner drives `stereomocap serve` on loopback ports; REST responses are
# validated against proto/openapi.yaml and WebSocket messages against proto/ws/*.schema.json (ajv).
find_program(SMC_NODE node)
if(SMC_NODE)
  add_test(NAME server_e2e COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/node/run.sh)
  set_tests_properties(server_e2e PROPERTIES LABELS "e2e" TIMEOUT 600 RUN_SERIAL TRUE
    ENVIRONMENT "SMC_BINARY=$<TARGET_FILE:stereomocap>;SMC_PROTO_DIR=${PROJECT_SOURCE_DIR}/proto;SMC_BUNDLED_RECORDING=${PROJECT_SOURCE_DIR}/recordings/sample")
else()
  message(WARNING "node not found: the server end-to-end tests are not registered")
endif()
