ira_add_test(cli DEPS ira::core)
