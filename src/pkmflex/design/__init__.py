"""Design tools: workspace maps, design tables, the metrics of a sweep and the sweep itself."""
