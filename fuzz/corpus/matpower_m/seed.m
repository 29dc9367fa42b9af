function mpc = seed
% a three-bus seed written for the fuzz target
mpc.version = '2';
mpc.baseMVA = 100;
mpc.bus = [
	1	3	0	0	0	0	1	1.02	0	230	1	1.1	0.9;
	2	2	10	5	0	2	1	1	0	230	1	1.1	0.9;
	3	1	20, 8, 1, 0, 2, 1, -1, 230, 1, 1.1, ...
	0.9
];
mpc.gen = [
	1	20	0	99	-99	1.02	100	1	50	0	0;
	2	10	0	99	-99	1.01	80	1	50	0;
];
mpc.branch = [
	1	2	0.01	0.1	0.02	100	0	0	0	0	1	-360	360;
	2	3	0.01	0.1	0	0	0	0	1.05	3	1;
];
mpc.gencost = [ 2 0 0 3 0.1 1 0; ];
