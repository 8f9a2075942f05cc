# Nothing but a comment: an empty scene lacks the required keys.
