"""Campaigns: encounter sets flown by every method side by side, on Dask, into Parquet."""
