target_sources(andi_lib PRIVATE html.cpp json_text.cpp number_text.cpp text_file.cpp)
