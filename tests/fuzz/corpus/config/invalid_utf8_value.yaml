methods: 'fhœ•f,seq--am'
