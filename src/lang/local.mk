# lang module: add its sources here
