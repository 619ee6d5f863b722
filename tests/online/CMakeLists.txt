artis_add_test(MODULE online NAME online_recognizer LINK artis::similarity artis::matching Threads::Threads)
artis_add_test(MODULE online NAME anticipation)
