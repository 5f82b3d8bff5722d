andi_part(core SOURCES html.cpp json_text.cpp number_text.cpp text_file.cpp
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
