ira_add_library(correspond DEPS ira::flow ira::image ira::mesh ira::face ira::core PRIVATE_DEPS opencv_core opencv_imgproc TBB::tbb)
