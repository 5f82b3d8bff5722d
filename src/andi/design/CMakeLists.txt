andi_part(design
  SOURCES output_structure.cpp discretization.cpp reference_model.cpp control_law.cpp observer.cpp linear_design.cpp
          adaptive_loop.cpp f15_channels.cpp
  PUBLIC core PRIVATE linalg)
