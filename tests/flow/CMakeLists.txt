ira_add_test(flow DEPS ira::flow ira::image)
