target_sources(andi_tests PRIVATE test_error.cpp test_html.cpp test_json_text.cpp test_text_file.cpp)
