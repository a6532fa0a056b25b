"""The studies: each a folder with its study (runs episodes or training through ``agents``, writes records) and
its report (renders those records; it imports nothing of the study). Run from the repository root, for
example ``python -m studies.authority.study``. Nothing in ``rhes_gym`` or ``agents`` imports a study."""


def study_note() -> str:
    """The line under a study report's title: it is dated, and it is not the software's documentation."""
    import time

    from rhes_gym import __version__

    return (f"*A dated study report ({time.strftime('%Y-%m-%d')}, rhes-gym {__version__}): one study's findings "
            "with its command and records, not the software's documentation.*")
