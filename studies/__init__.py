"""The studies: each a folder with its study (runs episodes or training through ``agents``, writes records) and
its report (renders those records; it imports nothing of the study). Run from the repository root, for
example ``python -m studies.authority.study``. Nothing in ``rhes_gym`` or ``agents`` imports a study."""
