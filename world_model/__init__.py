"""The robot's beliefs: arena description, items with provenance, updates, queries, persistence (no ROS)."""
