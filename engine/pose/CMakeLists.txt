# grove_pose: image -> BODY_25 keypoints (TFJS MoveNet/BlazePose on LibTorch, OpenPose JSON)
# -> main skeleton -> body-centric joint angles -> retargeted 16-joint vector, debug images.
# LibTorch is private: only tfjs_graph.cpp and tfjs_ops.cpp include it.
# OpenCV's dnn module runs OpenPose's caffe network (openpose_caffe_detector.cpp).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs dnn)
grove_library(pose TORCH grove::reward ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
target_include_directories(grove_pose PUBLIC ${OpenCV_INCLUDE_DIRS})
