{[name]: a}
