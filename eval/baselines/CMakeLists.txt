# The baselines on rendered corridors (needs OSMesa: label render).
lineseg_add_test(eval/baselines baselines_render SOURCES baselines_render_test.cc
  DEPS lineseg_segmenter_baselines lineseg_segmenter_preprocess lineseg_render_test_worlds
  LABELS render)
