ira_add_library(core DEPS Eigen3::Eigen nlohmann_json::nlohmann_json spdlog::spdlog PRIVATE_DEPS TBB::tbb)
target_compile_definitions(ira_core PRIVATE IRA_VERSION_STRING="${PROJECT_VERSION}")
