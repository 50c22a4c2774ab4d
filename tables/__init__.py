"""slipzone.tables: the shipped netCDF tables (package data)."""
