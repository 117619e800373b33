scenes: [medium]
axes: {task: [put the apple on the table, wash the apple]}
