"""Views of a train and its results: mode labels, drawings, plots and LaTeX."""
