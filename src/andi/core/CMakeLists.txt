target_sources(andi_lib PRIVATE json_text.cpp number_text.cpp text_file.cpp)
