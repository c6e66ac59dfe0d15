# shapes module: add its sources here
