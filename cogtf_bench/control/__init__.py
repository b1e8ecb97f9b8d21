"""Controllers that turn a path into steer/throttle/brake."""
