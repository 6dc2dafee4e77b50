ira_add_test(mesh DEPS ira::mesh ira::image)
