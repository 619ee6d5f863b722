artis_add_test(MODULE pipeline NAME alignment)
artis_add_test(MODULE pipeline NAME evaluate_options)
artis_add_test(MODULE pipeline NAME evaluation_plan)
artis_add_test(MODULE pipeline NAME fixed_lag LINK artis::synth nlohmann_json::nlohmann_json)
