artis_add_test(MODULE similarity NAME cosine_similarity)
