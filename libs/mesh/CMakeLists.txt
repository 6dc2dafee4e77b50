ira_add_library(mesh DEPS ira::core
                PRIVATE_DEPS meshoptimizer::meshoptimizer embree TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
