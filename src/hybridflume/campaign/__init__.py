"""Campaigns: parameter sweeps and random-phase ensembles of one base case, run on Dask
(`hybridflume sweep`): the file (spec), the execution (sweep), the table (results) and the
report page (report)."""
