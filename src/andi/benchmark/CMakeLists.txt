target_sources(andi_lib PRIVATE wing_rock.cpp first_order_shl.cpp)
