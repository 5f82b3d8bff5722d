andi_part(ndi SOURCES plant.cpp PUBLIC core)
