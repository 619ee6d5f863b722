methods: 'fhdof,seqslam'
