set terminal pngcairo size 900,540 font 'sans,11'
set output 'scaling.png'
set logscale xy
set xlabel 'contour points'
set ylabel 'median time (ms)'
set key top left
set grid
set title 'Time against contour points'
plot 'scaling.dat' using 1:2 with linespoints lw 2 title 'paperfold, cylinder', '' using 1:3 with linespoints lw 2 title 'hole filling (CGAL), cylinder', '' using 1:4 with linespoints lw 2 title 'spring sheet, cylinder', '' using 1:5 with linespoints lw 2 dt 2 title 'paperfold, star-cylinder (non-convex)', '' using 1:6 with linespoints lw 2 dt 3 title 'paperfold, curved fold'
unset logscale
set output 'distance.png'
set logscale y
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set boxwidth 0.9
set xlabel ''
set ylabel 'two-sided max distance (% of diagonal)'
set xtics rotate by -20
set yrange [0.0001:*]
set title 'Distance to the true sheet at about 128 contour points'
plot 'distance.dat' using ($2 > 0 ? $2 : 0.0001):xtic(1) title 'paperfold', '' using 3 title 'hole filling (CGAL)', '' using 4 title 'spring sheet'
