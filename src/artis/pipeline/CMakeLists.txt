artis_add_library(NAME pipeline
  SRCS evaluate_options.cc alignment.cc pair_result.cc method_summary.cc extraction_task.cc
       pair_task.cc evaluation_plan.cc evaluation_report.cc evaluate_dataset.cc
  PUBLIC_LINK artis::io artis::features artis::matching artis::eval artis::online artis::util
  PRIVATE_LINK artis::deep artis::hands artis::vis nlohmann_json::nlohmann_json)
