# eval: see ARCHITECTURE.md. Bottom to top: metrics (pure), datasets (readers), runs.
add_subdirectory(metrics)
add_subdirectory(oracle)
add_subdirectory(datasets)
add_subdirectory(bench)
add_subdirectory(baselines)
add_subdirectory(lines)
add_subdirectory(suite)
add_subdirectory(golden)
