rocket_add_test(test_comm SOURCES test_frame_codec.cpp)
