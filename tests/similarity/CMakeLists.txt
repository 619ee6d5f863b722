artis_add_test(MODULE similarity NAME cosine_similarity)
artis_add_test(MODULE similarity NAME difference_matrix)
artis_add_test(MODULE similarity NAME contrast_enhancement)
artis_add_test(MODULE similarity NAME gemm)
