ira_add_library(flow DEPS ira::image ira::core PRIVATE_DEPS opencv_core opencv_imgproc opencv_video opencv_optflow TBB::tbb)
