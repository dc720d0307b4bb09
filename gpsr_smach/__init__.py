"""The GPSR executor: plan compiler, executor node and dialogue, introspection, tracing, CLI."""
