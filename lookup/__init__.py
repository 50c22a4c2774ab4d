"""slipzone.lookup: light runtime lookup of the shipped tables.

Imports only numpy and netCDF4 (never scipy, xarray, matplotlib or the
generator), so that design checks start fast.
"""
