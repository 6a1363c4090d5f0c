"""Tables on disk: CSV, Parquet and ``.npz``, written at once or in pieces, and read back."""
