ira_add_test(face DEPS ira::face ira::mesh ira::image)
