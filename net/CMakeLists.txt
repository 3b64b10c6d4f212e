add_library(ponder_net INTERFACE)
target_link_libraries(ponder_net INTERFACE ponder_common Eigen3::Eigen)
