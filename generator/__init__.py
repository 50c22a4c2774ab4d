"""slipzone.generator: the offline physics of slip at the edge of a complete contact.

Data flows one way: :mod:`.wedge` (Williams algebra) -> :mod:`.eigen`
(eigen-solutions) -> kernels -> integral-equation solver -> tables.
Nothing is imported here so that ``slipzone.generator.cli`` starts fast.
"""
