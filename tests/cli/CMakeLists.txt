# Runs the built example programs on bad input (issue 7): non-zero exit, a message naming the
# file/line, element or flag, and no output left behind. Needs the examples.
if(TARGET symmat_eval AND TARGET symmat_optimize)
  symmat_add_test(test_cli cli_test.cc)
  target_link_libraries(test_cli PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(test_cli PRIVATE
    SYMMAT_EVAL_BIN="$<TARGET_FILE:symmat_eval>" SYMMAT_OPTIMIZE_BIN="$<TARGET_FILE:symmat_optimize>")
  add_dependencies(test_cli symmat_eval symmat_optimize)
endif()
