andi_part(benchmark SOURCES wing_rock.cpp first_order_shl.cpp PUBLIC design ndi nn PRIVATE core)
