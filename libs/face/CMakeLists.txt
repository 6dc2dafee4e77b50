ira_add_library(face DEPS ira::mesh ira::image ira::core PRIVATE_DEPS TBB::tbb TinyGLTF::TinyGLTF)
# Source path of the shipped, user-editable ARKit -> ICT table (see arkit_mapping.h).
target_compile_definitions(ira_face PRIVATE IRA_FACE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
