#fopen F "/etc/povtrace-test.txt" write
