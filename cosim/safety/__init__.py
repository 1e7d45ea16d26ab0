"""The safety rule's geometry: centre distances and footprint overlap of vehicle pairs."""
