# scenegen: see ARCHITECTURE.md
