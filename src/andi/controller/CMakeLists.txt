# Section IV's output-feedback adaptive controller as one frame (dsn~fig1-frame-order~1).
andi_part(controller SOURCES output_feedback_controller.cpp PUBLIC design ndi nn)
