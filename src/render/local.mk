# render module: add its sources here
