# Section IV's output-feedback adaptive controller as one frame (dsn~fig1-frame-order~1).
target_sources(andi_lib PRIVATE output_feedback_controller.cpp)
