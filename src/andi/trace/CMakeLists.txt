andi_part(trace SOURCES model.cpp spec_parser.cpp tag_scanner.cpp checker.cpp report.cpp
  PUBLIC nlohmann_json::nlohmann_json PRIVATE core)
