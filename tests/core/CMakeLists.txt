ira_add_test(core DEPS ira::core)
