// Implementation lands with the foundation commit.
