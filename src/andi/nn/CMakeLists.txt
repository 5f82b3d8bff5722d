andi_part(nn SOURCES shl_network.cpp weight_laws.cpp approximation_error.cpp input_history.cpp
  PUBLIC core PRIVATE linalg)
