target_sources(andi_lib PRIVATE nlp.cpp worst_case.cpp theorem1.cpp design_search.cpp assumptions.cpp direct_bound.cpp)
