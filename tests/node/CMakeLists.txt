# The nodes' edge checks (pure, no DDS).
swarmsim_add_test(test_node_edge SOURCES test_edge.cpp LIBS swarmsim_node LABELS unit)
