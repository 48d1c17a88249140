# segmenter: see ARCHITECTURE.md
