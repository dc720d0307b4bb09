"""Command understanding: arena vocabulary, grammar, tokens and templates to a task list (no ROS)."""
