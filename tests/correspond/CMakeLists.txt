ira_add_test(correspond DEPS ira::correspond ira::flow ira::face ira::mesh ira::image)
