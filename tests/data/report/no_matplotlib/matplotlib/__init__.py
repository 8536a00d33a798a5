# Stands in for a Python without matplotlib (tests/report_cli_tests.cmake): first on PYTHONPATH,
# it makes `import matplotlib` fail as it does where python3-matplotlib is not installed.
raise ImportError("No module named 'matplotlib' (simulated by drivesweep's tests)")
