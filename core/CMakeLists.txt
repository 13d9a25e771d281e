# ricecal_core: see ../shared/DESIGN.md §2. (Filled in by its issue.)
