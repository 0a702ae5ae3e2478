"""Analysis over the store's answers: the thesis' report, its figures and comparison tables."""
