# eval: see ARCHITECTURE.md. Bottom to top: metrics (pure), datasets (readers), runs.
add_subdirectory(metrics)
add_subdirectory(datasets)
add_subdirectory(speed)
add_subdirectory(line_eval)
add_subdirectory(suite)
add_subdirectory(golden)
add_subdirectory(report)
