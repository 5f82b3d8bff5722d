andi_part(stability SOURCES nlp.cpp worst_case.cpp theorem1.cpp design_search.cpp assumptions.cpp direct_bound.cpp
  PUBLIC core design ndi nn PRIVATE linalg PkgConfig::IPOPT)
