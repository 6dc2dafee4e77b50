# The speech capture of flow_graph_data_test.cpp (~45 s to render and build) and the short
# capture of solve_data_test.cpp are shared by their tests: one process per group.
ira_add_test(capture DEPS ira::capture ira::render ira::flow ira::face ira::video ira::image ira::core
             DATA_GROUPS "FlowGraphSpeech=FlowGraphSpeech.*:FlowGraphConfidence.NccFlagsFlowFailuresOnStaticDynamicPairs"
                         "SolveSpeech=SolveSpeech.*")
