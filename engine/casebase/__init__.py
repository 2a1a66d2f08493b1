"""The Robot Task Case Database (RTCD): case files on disk, atomic writes, the cached index."""
