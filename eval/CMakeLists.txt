# eval: see ARCHITECTURE.md
