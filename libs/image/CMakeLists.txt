ira_add_library(image DEPS ira::core PRIVATE_DEPS OpenImageIO::OpenImageIO)
