# The wire protocol between actors and the learner (ponder.proto) and the
# state a run saves to resume (checkpoint.proto: training; resume_point.proto:
# the learner's session). Generated code lands in
# build/proto/ so sources include it as "proto/ponder.pb.h".
add_library(ponder_proto ponder.proto checkpoint.proto resume_point.proto)
target_link_libraries(ponder_proto PUBLIC ponder_base protobuf::libprotobuf)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/proto)
protobuf_generate(TARGET ponder_proto LANGUAGE cpp
                  PROTOC_OUT_DIR ${CMAKE_BINARY_DIR}/proto)
