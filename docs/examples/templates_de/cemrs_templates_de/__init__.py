"""Template pack ``de``: German wording of CE-MRS explanations (an example pack)."""
