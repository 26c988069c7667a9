"""Certification on a Dask cluster: one task per plan file (the workers need the ics module)."""


def _certify_one(path, exact_only):
    import ics
    return ics.certify_files([path], 1, exact_only)[0]


def certify_many(paths, client, exact_only=False):
    """Certifies every plan file on the workers of a dask.distributed Client; records in input
    order (file, verdict, first failure, steps, seconds, exit status)."""
    futures = client.map(_certify_one, list(paths), exact_only=exact_only, pure=False)
    return client.gather(futures)
