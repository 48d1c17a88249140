# bench: see ARCHITECTURE.md
