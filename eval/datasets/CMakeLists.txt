lineseg_add_library(eval_datasets SOURCES line_dataset.cc DEPS lineseg_core)

lineseg_add_test(eval/datasets SOURCES line_dataset_test.cc DEPS lineseg_eval_datasets)
