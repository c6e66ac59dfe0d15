# image module: add its sources here
