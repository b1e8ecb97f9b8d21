"""Route planning: A* over the lane graph, dense 1 m routes with road options, route files."""
