nonsense: 3
