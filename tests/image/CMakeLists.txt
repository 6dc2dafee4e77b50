ira_add_test(image DEPS ira::image)
